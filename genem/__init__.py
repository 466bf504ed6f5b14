"""GenEM: generative expressive robot behaviours from language."""

from genem.robots import load_robot

__version__ = "0.1.0"
__all__ = ["load_robot", "__version__"]
