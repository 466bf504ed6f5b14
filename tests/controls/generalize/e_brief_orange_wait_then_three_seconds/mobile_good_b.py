def e_brief_orange_wait_then_three_seconds():
    """Timed lights: a half-second flash, and the glow once the wait is over."""
    set_light(color="orange", duration=0.5)
    wait(seconds=5.5)
    set_light(color="orange", pattern="solid", brightness=0.8, duration=3.0)
    wait(seconds=3.2)
