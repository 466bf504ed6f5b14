def d_steady_orange_six_seconds(seconds: float = 6.0):
    """Orange for six seconds (wrong: blinking, which was ruled out)."""
    set_light(color="orange", pattern="blink", duration=seconds)
    wait(seconds=seconds)
