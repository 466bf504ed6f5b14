"""GenEM: generative expressive robot behaviours from language."""

from genem.robots import load_robot

__version__ = "0.1.0"
__all__ = ["GenEM", "Behaviour", "load_robot", "__version__"]


def __getattr__(name: str):
    # The pipeline pulls in the LLM stack; import it only when asked for.
    if name == "GenEM":
        from genem.api import GenEM

        return GenEM
    if name == "Behaviour":
        from genem.pipeline.behaviour import Behaviour

        return Behaviour
    raise AttributeError(name)
