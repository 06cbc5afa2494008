from springbok._springbok import *  # noqa: F401,F403
from springbok._springbok import __version__ as __version__
