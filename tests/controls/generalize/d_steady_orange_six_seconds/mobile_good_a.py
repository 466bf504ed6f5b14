def d_steady_orange_six_seconds(seconds: float = 6.0):
    """A solid orange light that turns itself off after six seconds."""
    set_light(color="orange", pattern="solid", duration=seconds)
    wait(seconds=seconds)
