"""springbok from Python: spring-mass soft robots, simulated and evolved.

    import springbok
    scene = springbok.Scene.from_file("scenes/walking_cube.toml")
    result = springbok.simulate(scene, duration=2.0)
    result.displacement, result.positions.shape, result.ledger["total"]

The compiled engine is springbok._springbok; docs/PYTHON.md has the guide and
examples, and help() of each name its arguments and units.
"""
from springbok._springbok import *  # noqa: F401,F403
from springbok._springbok import __version__  # noqa: F401
