def c_blink_red_three_seconds_then_blue():
    """Red for three seconds, then blue (wrong: a steady red, no blinking)."""
    set_light(color="red", pattern="solid", duration=3.0)
    wait(seconds=3.0)
    set_light(color="blue", pattern="solid")
    wait(seconds=1.0)
