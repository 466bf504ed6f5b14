"""GenEM Studio: the whole loop in the browser (`genem studio`): instruct, watch in 3D, shape with sliders and
words, keep as learned skills. ``create_app`` builds the ASGI app; genem.studio.server has the API."""

from genem.studio.server import create_app, make_server

__all__ = ["create_app", "make_server"]
