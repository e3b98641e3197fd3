"""The corridor's SUMO network: plain inputs, ``netconvert`` build, cache, and the traffic errors.

The corridor is described by the plain SUMO files in ``data/corridor/`` (nodes, edges,
connections, signal plans, demand; see its README).  :func:`build_network` runs SUMO's
``netconvert`` on them once and caches the ``.net.xml``; :func:`corridor_files` returns the two
files a simulation loads.  The simulation itself is :mod:`hevptm.sim.sumo`.

Cache
-----
Built networks are kept in :func:`default_cache_dir`: ``$HEVPTM_CACHE_DIR/corridor`` if that variable is
set, else ``$XDG_CACHE_HOME/hevptm/corridor`` (default ``~/.cache/hevptm/corridor``).  The file
name carries a hash of the plain inputs and of the SUMO version, so an edited input is rebuilt
and concurrent users never collide; deleting the folder is always safe.

Errors
------
:class:`TrafficError` (a ``ValueError``) is the base of the traffic layer's errors; its message
is the one line a user should see.  :class:`CorridorFileError` names the offending file.
"""

from __future__ import annotations

import hashlib
import os
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import sumo

import hevptm.data

__all__ = [
    "CORRIDOR_DIR",
    "PLAIN_INPUTS",
    "ROUTES_FILE",
    "ECO_ROUTES",
    "TrafficError",
    "CorridorFileError",
    "CorridorFiles",
    "default_cache_dir",
    "build_network",
    "corridor_files",
    "route_speed_limit_mps",
    "sumo_binary",
    "check_xml",
    "cached_text_file",
]

#: Folder with the corridor's plain SUMO inputs.
CORRIDOR_DIR = Path(hevptm.data.__file__).resolve().parent / "corridor"
#: netconvert option → plain input file of the corridor (nodes, edges, connections, signals).
PLAIN_INPUTS = {
    "--node-files": "corridor.nod.xml",
    "--edge-files": "corridor.edg.xml",
    "--connection-files": "corridor.con.xml",
    "--tllogic-files": "corridor.tll.xml",
}
_PLAIN_ROOTS = {
    "--node-files": "nodes",
    "--edge-files": "edges",
    "--connection-files": "connections",
    "--tllogic-files": "tlLogics",
}
#: Background demand and vehicle types of the corridor.
ROUTES_FILE = "corridor.rou.xml"
#: Route ids for eco vehicles driving the whole arterial, by direction.
ECO_ROUTES = {"eb": "eco_eb", "wb": "eco_wb"}
#: netconvert's default lane speed when an edge has none [m/s].
_NETCONVERT_DEFAULT_SPEED_MPS = 13.89


class TrafficError(ValueError):
    """Base class of the traffic co-simulation errors; the message is meant for the user."""


class CorridorFileError(TrafficError):
    """A corridor input file is missing, malformed or rejected by SUMO.

    Attributes
    ----------
    path : pathlib.Path
        The offending file.
    """

    def __init__(self, path: Path | str, reason: str):
        self.path = Path(path)
        super().__init__(f"{self.path}: {reason}")


def sumo_binary(name: str) -> str:
    """Path of a SUMO executable (``sumo``, ``netconvert``) from the installed eclipse-sumo."""
    candidate = Path(sumo.SUMO_HOME) / "bin" / name
    if candidate.exists():
        return str(candidate)
    home = os.environ.get("SUMO_HOME")
    if home and (Path(home) / "bin" / name).exists():
        return str(Path(home) / "bin" / name)
    raise TrafficError(f"SUMO executable {name!r} not found under {sumo.SUMO_HOME}/bin or $SUMO_HOME/bin")


def check_xml(path: Path, root_tag: str) -> ET.Element:
    """The root of ``path``; :class:`CorridorFileError` unless it is well-formed XML with ``root_tag``."""
    path = Path(path)
    if path.is_dir():
        raise CorridorFileError(path, "is a directory, expected a file")
    if not path.is_file():
        raise CorridorFileError(path, "file not found")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise CorridorFileError(path, f"malformed XML ({exc})") from exc
    if root.tag != root_tag:
        raise CorridorFileError(path, f"root element is <{root.tag}>, expected <{root_tag}>")
    return root


def default_cache_dir() -> Path:
    """Folder of the built networks (see the module notes; ``HEVPTM_CACHE_DIR`` overrides it)."""
    env = os.environ.get("HEVPTM_CACHE_DIR")
    base = Path(env) if env else Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "hevptm"
    return base / "corridor"


def cached_text_file(text: str, prefix: str, suffix: str, cache_dir: Path | str | None = None) -> Path:
    """``text`` written once into the network cache (``cache_dir`` or :func:`default_cache_dir`), named
    ``{prefix}-{content hash}{suffix}``; written atomically, rewritten only if its content differs."""
    folder = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    folder.mkdir(parents=True, exist_ok=True)
    out = folder / f"{prefix}-{hashlib.sha256(text.encode()).hexdigest()[:16]}{suffix}"
    if not out.is_file() or out.read_text(encoding="utf-8") != text:
        fd, tmp = tempfile.mkstemp(suffix=suffix, dir=folder)
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.replace(tmp, out)
    return out


def _check_signals(roots: dict[str, ET.Element], inputs: dict[str, Path]) -> None:
    """The corridor needs signalized intersections: nodes of type traffic_light and their plans."""
    nodes = inputs["--node-files"]
    tll = inputs["--tllogic-files"]
    signalized = [n.get("id") for n in roots["--node-files"].iter("node") if n.get("type") == "traffic_light"]
    if not signalized:
        raise CorridorFileError(nodes, "no signalized intersection (no node with type=\"traffic_light\"); "
                                       "the corridor study needs at least one")
    plans = {lg.get("id") for lg in roots["--tllogic-files"].iter("tlLogic")}
    if not plans:
        raise CorridorFileError(tll, "no signal plan (<tlLogic>); every signalized intersection needs one")
    tls_of = {n.get("id"): n.get("tl") or n.get("id") for n in roots["--node-files"].iter("node")
              if n.get("type") == "traffic_light"}
    missing = sorted(t for t in tls_of.values() if t not in plans)
    if missing:
        raise CorridorFileError(tll, f"no signal plan (<tlLogic>) for the signal(s) {missing} of {nodes.name}")


def _digest_file(path: Path) -> Path:
    """The sidecar holding the SHA-256 of a built network, written when netconvert built it."""
    return path.with_name(path.name + ".sha256")


def _network_damage(path: Path) -> str:
    """Why the cached network ``path`` cannot be given to SUMO ('' if it can): its content differs from
    the hash recorded when it was built, or (no hash recorded) it is truncated, not XML, or holds no
    edge, junction or signal plan (SUMO crashes on a valid but empty ``<net></net>``)."""
    try:
        data = path.read_bytes()
    except OSError as exc:
        return f"unreadable ({exc.strerror})"
    side = _digest_file(path)
    if side.is_file():
        if side.read_text(encoding="utf-8", errors="replace").strip() != hashlib.sha256(data).hexdigest():
            return "its content differs from the network that was built: truncated or edited"
        return ""
    if b"</net>" not in data[-64:]:
        return "truncated"
    try:
        root = ET.fromstring(data)
    except ET.ParseError as exc:
        return f"malformed XML ({exc})"
    missing = [tag for tag in ("edge", "junction", "tlLogic") if root.find(tag) is None]
    if root.tag != "net" or missing:
        return f"no <{'>, <'.join(missing) or 'net'}> in it (an empty or foreign network)"
    return ""


def build_network(
    plain_dir: Path | str = CORRIDOR_DIR,
    cache_dir: Path | str | None = None,
    rebuild: bool = False,
) -> Path:
    """Build the corridor ``.net.xml`` from the plain inputs with ``netconvert`` (cached).

    Parameters
    ----------
    plain_dir : path
        Folder holding the plain files of :data:`PLAIN_INPUTS`.
    cache_dir : path, optional
        Where the built network is kept; default :func:`default_cache_dir`.
    rebuild : bool
        Build even if a cached network exists.

    Returns
    -------
    pathlib.Path
        The network file.

    Raises
    ------
    CorridorFileError
        If a plain input is missing or malformed, defines no signalized intersection (names
        that file), or ``netconvert`` rejects the inputs (names the folder and files and quotes
        netconvert's error, which names the offending element); or the cached network is
        damaged (names it and says that the cache may be deleted).
    """
    plain_dir = Path(plain_dir)
    inputs = {opt: plain_dir / name for opt, name in PLAIN_INPUTS.items()}
    digest = hashlib.sha256(str(getattr(sumo, "__version__", "")).encode())
    roots = {}
    for opt, path in inputs.items():
        roots[opt] = check_xml(path, _PLAIN_ROOTS[opt])
        digest.update(path.read_bytes())
    _check_signals(roots, inputs)
    folder = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise CorridorFileError(folder, f"cannot create the network cache ({exc.strerror}); set HEVPTM_CACHE_DIR "
                                        "to a writable folder") from exc
    out = folder / f"corridor-{digest.hexdigest()[:16]}.net.xml"
    if out.exists() and not rebuild:
        damage = _network_damage(out)
        if damage:
            raise CorridorFileError(out, f"the cached network is damaged ({damage}); delete it or the cache folder "
                                         f"{folder} (set HEVPTM_CACHE_DIR to move it) and run again: it is rebuilt "
                                         "from data/corridor")
        return out
    fd, tmp = tempfile.mkstemp(suffix=".net.xml", dir=folder)
    os.close(fd)
    cmd = [sumo_binary("netconvert")]
    for opt, path in inputs.items():
        cmd += [opt, str(path)]
    cmd += ["--output-file", tmp, "--no-turnarounds", "true", "--no-warnings", "true"]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    if proc.returncode != 0:
        os.unlink(tmp)
        message = (proc.stderr or proc.stdout).strip()
        named = [p for p in inputs.values() if p.name in message]
        files = ", ".join(p.name for p in inputs.values())
        raise CorridorFileError(
            named[0] if named else plain_dir, f"netconvert rejected the plain inputs ({files}): {message}"
        )
    sha = hashlib.sha256(Path(tmp).read_bytes()).hexdigest()
    side_tmp = _digest_file(Path(tmp))
    side_tmp.write_text(sha + "\n", encoding="utf-8")
    os.replace(side_tmp, _digest_file(out))  # the hash first: a network without its hash is checked by content
    os.replace(tmp, out)
    return out


@dataclass(frozen=True)
class CorridorFiles:
    """Input files of one corridor simulation.

    Attributes
    ----------
    net : pathlib.Path
        SUMO network (``.net.xml``), including the fixed-time signal plans.
    routes : pathlib.Path
        Background demand, vehicle types and eco routes (``.rou.xml``).
    eco_routes_file : pathlib.Path or None
        On a user's network: the eco vehicles' type and route, loaded after ``routes``
        (:func:`hevptm.sim.network.network_files`); None on the built-in corridor.
    eco_route : hevptm.sim.network.EcoRoute or None
        On a user's network: the eco route, its signals, geometry and elevation; None on the
        built-in corridor.
    """

    net: Path
    routes: Path
    eco_routes_file: Path | None = None
    eco_route: object = None

    @property
    def on_network(self) -> bool:
        """Whether these are a user's network (``--net``), not the built-in corridor."""
        return self.eco_route is not None


def corridor_files(plain_dir: Path | str = CORRIDOR_DIR, cache_dir: Path | str | None = None) -> CorridorFiles:
    """Build (or reuse) the network and return the corridor's simulation inputs.

    Parameters
    ----------
    plain_dir : path
        Folder with the plain inputs and ``corridor.rou.xml``.
    cache_dir : path, optional
        Passed to :func:`build_network`.
    """
    return CorridorFiles(build_network(plain_dir, cache_dir), Path(plain_dir) / ROUTES_FILE)


def route_speed_limit_mps(direction: str = "eb", plain_dir: Path | str = CORRIDOR_DIR) -> float:
    """Highest speed limit along an eco route, from the plain inputs [m/s].

    Parameters
    ----------
    direction : {"eb", "wb"}
    plain_dir : path
        Folder with ``corridor.edg.xml`` and ``corridor.rou.xml``.
    """
    if direction not in ECO_ROUTES:
        raise ValueError(f"direction must be one of {sorted(ECO_ROUTES)}, got {direction!r}")
    plain_dir = Path(plain_dir)
    routes_path = plain_dir / ROUTES_FILE
    edges_path = plain_dir / PLAIN_INPUTS["--edge-files"]
    route = check_xml(routes_path, "routes").find(f"route[@id='{ECO_ROUTES[direction]}']")
    if route is None or not route.get("edges"):
        raise CorridorFileError(routes_path, f"no route with id {ECO_ROUTES[direction]!r} (the eco route, {direction})")
    speeds = {e.get("id"): float(e.get("speed", _NETCONVERT_DEFAULT_SPEED_MPS))
              for e in check_xml(edges_path, "edges").iter("edge")}
    unknown = [e for e in route.get("edges").split() if e not in speeds]
    if unknown:
        raise CorridorFileError(routes_path, f"route {ECO_ROUTES[direction]!r} uses edges {unknown} that "
                                             f"{edges_path.name} does not define")
    return max(speeds[e] for e in route.get("edges").split())
