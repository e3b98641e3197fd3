from . import ipopt_bridge  # noqa: F401
from . import ipopt_contrib  # noqa: F401
