from . import ipopt_bridge  # noqa: F401
