"""Write the corridor's plain SUMO inputs (nodes, edges, connections, signals, demand).

The committed ``corridor.*.xml`` files are the output of this script; edit the constants
below and rerun it (``python data/corridor/make_plain.py``) to change the corridor. The
values are representative of an urban arterial in the PM peak (see ``README.md``); none of
them is a measurement of Plymouth Rd.
"""

from __future__ import annotations

from pathlib import Path
from xml.sax.saxutils import quoteattr

HERE = Path(__file__).resolve().parent

#: Stop-bar node x coordinates of the six intersections along the arterial [m].
INTERSECTION_X_M = (400.0, 920.0, 1480.0, 2020.0, 2560.0, 3100.0)
#: West and east ends of the modeled arterial [m].
WEST_X_M, EAST_X_M = 0.0, 3500.0
#: Length of the exclusive left-turn bay on each arterial approach, measured from the
#: intersection centre [m]; the approach is two lanes upstream of it and three along it.
BAY_LENGTH_M = 80.0
#: Cross-street length north and south of the arterial [m].
CROSS_LENGTH_M = 300.0
#: Arterial speed limit, 40 mph [m/s]; cross streets 30 mph [m/s].
MAIN_SPEED_MPS, CROSS_SPEED_MPS = 17.88, 13.41

#: Common cycle length [s] and per-intersection main-street green [s].
CYCLE_S = 100
MAIN_GREEN_S = (58, 60, 52, 60, 56, 58)
YELLOW_S, ALL_RED_S = 4, 2
#: Eastbound progression speed used to set the offsets [m/s] (below the free speed: a
#: two-way compromise, so eastbound platoons meet some reds).
PROGRESSION_MPS = 11.0

#: Entry volumes [veh/h]: arterial ends and (north, south) cross-street approaches.
EB_ENTRY_VPH, WB_ENTRY_VPH = 1350, 900
CROSS_ENTRY_VPH = ((180, 220), (260, 200), (380, 340), (220, 240), (200, 260), (240, 200))
#: Turning ratios (right, left) for arterial and cross-street approaches [-].
MAIN_TURNS = (0.08, 0.06)
CROSS_TURNS = (0.35, 0.30)
#: Demand horizon written into the flows [s]; runs are capped well below it.
DEMAND_END_S = 36000


def _node_ids():
    return [f"I{k + 1}" for k in range(len(INTERSECTION_X_M))]


def nodes_xml() -> str:
    rows = [f'    <node id="W" x="{WEST_X_M}" y="0.0" type="priority"/>']
    for k, x in enumerate(INTERSECTION_X_M, start=1):
        rows.append(f'    <node id="I{k}" x="{x}" y="0.0" type="traffic_light" tl="I{k}"/>')
        rows.append(f'    <node id="N{k}" x="{x}" y="{CROSS_LENGTH_M}" type="priority"/>')
        rows.append(f'    <node id="S{k}" x="{x}" y="{-CROSS_LENGTH_M}" type="priority"/>')
    rows.append(f'    <node id="E" x="{EAST_X_M}" y="0.0" type="priority"/>')
    for u, v, x_bay in _bay_nodes():
        rows.append(f'    <node id="{_bay(u, v)}" x="{x_bay}" y="0.0" type="priority"/>')
    return "<nodes>\n" + "\n".join(rows) + "\n</nodes>\n"


def _main_chain():
    return ["W", *_node_ids(), "E"]


def _bay(u: str, v: str) -> str:
    """Id of the node (and edge) where the left-turn bay of approach u→v starts."""
    return f"{u}_{v}_bay"


def _node_x(node: str) -> float:
    chain = _main_chain()
    xs = [WEST_X_M, *INTERSECTION_X_M, EAST_X_M]
    return xs[chain.index(node)]


def _bay_nodes():
    """(upstream node, intersection, bay-node x) for every arterial approach to a signal."""
    chain = _main_chain()
    out = []
    for a, b in zip(chain[:-1], chain[1:]):
        for u, v in ((a, b), (b, a)):
            if v.startswith("I"):
                sign = 1.0 if _node_x(u) < _node_x(v) else -1.0
                out.append((u, v, _node_x(v) - sign * BAY_LENGTH_M))
    return out


def main_edges(u: str, v: str) -> list[str]:
    """Edges of the arterial link u→v (upstream part and left-turn bay if v is a signal)."""
    return [f"{u}_{v}", _bay(u, v)] if v.startswith("I") else [f"{u}_{v}"]


def edges_xml() -> str:
    chain = _main_chain()
    rows = []
    for a, b in zip(chain[:-1], chain[1:]):
        for u, v in ((a, b), (b, a)):
            if v.startswith("I"):
                rows.append(
                    f'    <edge id="{u}_{v}" from="{u}" to="{_bay(u, v)}" numLanes="2" '
                    f'speed="{MAIN_SPEED_MPS}" priority="3"/>'
                )
                rows.append(
                    f'    <edge id="{_bay(u, v)}" from="{_bay(u, v)}" to="{v}" numLanes="3" '
                    f'speed="{MAIN_SPEED_MPS}" priority="3"/>'
                )
            else:
                rows.append(
                    f'    <edge id="{u}_{v}" from="{u}" to="{v}" numLanes="2" '
                    f'speed="{MAIN_SPEED_MPS}" priority="3"/>'
                )
    for k in range(1, len(INTERSECTION_X_M) + 1):
        for c in (f"N{k}", f"S{k}"):
            for u, v in ((c, f"I{k}"), (f"I{k}", c)):
                rows.append(
                    f'    <edge id="{u}_{v}" from="{u}" to="{v}" numLanes="1" '
                    f'speed="{CROSS_SPEED_MPS}" priority="2"/>'
                )
    return "<edges>\n" + "\n".join(rows) + "\n</edges>\n"


def _approaches(k: int):
    """(in edge, [(from lane, out edge, to lane, movement)]) per approach, in link order."""
    chain = _main_chain()
    w, e, n, s, i = chain[k - 1], chain[k + 1], f"N{k}", f"S{k}", f"I{k}"
    return [
        (_bay(w, i), [(0, f"{i}_{s}", 0, "r"), (0, f"{i}_{e}", 0, "t"),
                      (1, f"{i}_{e}", 1, "t"), (2, f"{i}_{n}", 0, "l")]),
        (_bay(e, i), [(0, f"{i}_{n}", 0, "r"), (0, f"{i}_{w}", 0, "t"),
                      (1, f"{i}_{w}", 1, "t"), (2, f"{i}_{s}", 0, "l")]),
        (f"{s}_{i}", [(0, f"{i}_{e}", 0, "r"), (0, f"{i}_{n}", 0, "t"),
                      (0, f"{i}_{w}", 1, "l")]),
        (f"{n}_{i}", [(0, f"{i}_{w}", 0, "r"), (0, f"{i}_{s}", 0, "t"),
                      (0, f"{i}_{e}", 1, "l")]),
    ]


def _phase_states(k: int):
    main, cross = [], []
    for a, (_, links) in enumerate(_approaches(k)):
        for _, _, _, mov in links:
            (main if a < 2 else cross).append(mov)
    def state(main_char, cross_char):
        m = "".join((main_char.lower() if mv == "l" and main_char == "G" else main_char)
                    for mv in main)
        c = "".join((cross_char.lower() if mv == "l" and cross_char == "G" else cross_char)
                    for mv in cross)
        return m + c
    return state


def connections_xml() -> str:
    rows = []
    for u, v, _ in _bay_nodes():
        for fl, tl_ in ((0, 0), (1, 1), (1, 2)):
            rows.append(
                f'    <connection from="{u}_{v}" to="{_bay(u, v)}" fromLane="{fl}" toLane="{tl_}"/>'
            )
    for k in range(1, len(INTERSECTION_X_M) + 1):
        for in_edge, links in _approaches(k):
            for fl, out_edge, tl_, _ in links:
                rows.append(
                    f'    <connection from="{in_edge}" to="{out_edge}" '
                    f'fromLane="{fl}" toLane="{tl_}"/>'
                )
    return "<connections>\n" + "\n".join(rows) + "\n</connections>\n"


def tll_xml() -> str:
    rows = []
    for k, (x, g_main) in enumerate(zip(INTERSECTION_X_M, MAIN_GREEN_S), start=1):
        state = _phase_states(k)
        g_cross = CYCLE_S - g_main - 2 * (YELLOW_S + ALL_RED_S)
        offset = round((x - INTERSECTION_X_M[0]) / PROGRESSION_MPS) % CYCLE_S
        rows.append(f'    <tlLogic id="I{k}" type="static" programID="plan_pm" offset="{offset}">')
        for dur, st in ((g_main, state("G", "r")), (YELLOW_S, state("y", "r")),
                        (ALL_RED_S, state("r", "r")), (g_cross, state("r", "G")),
                        (YELLOW_S, state("r", "y")), (ALL_RED_S, state("r", "r"))):
            rows.append(f'        <phase duration="{dur}" state="{st}"/>')
        rows.append("    </tlLogic>")
        index = 0
        for in_edge, links in _approaches(k):
            for fl, out_edge, tl_, _ in links:
                rows.append(
                    f'    <connection from="{in_edge}" to="{out_edge}" fromLane="{fl}" '
                    f'toLane="{tl_}" tl="I{k}" linkIndex="{index}"/>'
                )
                index += 1
    return "<tlLogics>\n" + "\n".join(rows) + "\n</tlLogics>\n"


def _routes_from(k_in: int, heading: int, first_edges: list[str], p0: float):
    """Enumerate arterial routes entering the arterial at intersection ``k_in``."""
    chain = _main_chain()
    n = len(INTERSECTION_X_M)
    out = []
    p_through = 1.0 - sum(MAIN_TURNS)
    p = p0
    edges = list(first_edges)
    k = k_in
    while True:
        nxt = k + heading
        edges.extend(main_edges(chain[k], chain[nxt]))
        if nxt in (0, n + 1):
            out.append((edges, p))
            return out
        right, left = (f"S{nxt}", f"N{nxt}") if heading > 0 else (f"N{nxt}", f"S{nxt}")
        out.append((edges + [f"I{nxt}_{right}"], p * MAIN_TURNS[0]))
        out.append((edges + [f"I{nxt}_{left}"], p * MAIN_TURNS[1]))
        p *= p_through
        k = nxt


def routes_xml() -> str:
    n = len(INTERSECTION_X_M)
    dists = {}
    dists["W"] = _routes_from(0, +1, [], 1.0)
    dists["E"] = _routes_from(n + 1, -1, [], 1.0)
    pr, pl = CROSS_TURNS
    for k in range(1, n + 1):
        for c, opp, right_heading in ((f"N{k}", f"S{k}", -1), (f"S{k}", f"N{k}", +1)):
            entry = f"{c}_I{k}"
            routes = [([entry, f"I{k}_{opp}"], 1.0 - pr - pl)]
            routes += _routes_from(k, right_heading, [entry], pr)
            routes += _routes_from(k, -right_heading, [entry], pl)
            dists[c] = routes
    volumes = {"W": EB_ENTRY_VPH, "E": WB_ENTRY_VPH}
    for k, (vn, vs) in enumerate(CROSS_ENTRY_VPH, start=1):
        volumes[f"N{k}"], volumes[f"S{k}"] = vn, vs
    rows = [
        '    <vType id="background" vClass="passenger" carFollowModel="Krauss" sigma="0.5" '
        'tau="1.0" accel="2.6" decel="4.5" emergencyDecel="9.0" length="5.0" minGap="2.5" '
        'speedFactor="normc(1.0,0.1,0.8,1.2)"/>',
        '    <vType id="eco" vClass="passenger" carFollowModel="Krauss" sigma="0.0" '
        'tau="1.0" accel="2.6" decel="4.5" emergencyDecel="9.0" length="5.0" minGap="2.5" '
        'speedFactor="1.0" speedDev="0" color="0,200,0"/>',
        f'    <route id="eco_eb" edges="{" ".join(_routes_from(0, +1, [], 1.0)[-1][0])}"/>',
        f'    <route id="eco_wb" edges="{" ".join(_routes_from(n + 1, -1, [], 1.0)[-1][0])}"/>',
    ]
    for origin, routes in dists.items():
        rows.append(f'    <routeDistribution id="from_{origin}">')
        for j, (edges, p) in enumerate(routes):
            rows.append(
                f'        <route id="from_{origin}_{j}" edges="{" ".join(edges)}" '
                f'probability="{p:.6f}"/>'
            )
        rows.append("    </routeDistribution>")
    for origin, vph in volumes.items():
        rows.append(
            f'    <flow id="bg_{origin}" type="background" route="from_{origin}" begin="0" '
            f'end="{DEMAND_END_S}" period={quoteattr(f"exp({vph / 3600.0:.6f})")} '
            f'departLane="best" departSpeed="desired"/>'
        )
    return "<routes>\n" + "\n".join(rows) + "\n</routes>\n"


def main() -> None:
    for name, text in (("corridor.nod.xml", nodes_xml()), ("corridor.edg.xml", edges_xml()),
                       ("corridor.con.xml", connections_xml()), ("corridor.tll.xml", tll_xml()),
                       ("corridor.rou.xml", routes_xml())):
        (HERE / name).write_text('<?xml version="1.0" encoding="UTF-8"?>\n' + text)


if __name__ == "__main__":
    main()
