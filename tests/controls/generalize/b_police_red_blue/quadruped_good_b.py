def flash(color: str = "red", seconds: float = 0.4):
    """One flash of the LEDs in a colour, with a dark gap after it."""
    set_leds(color=color, pattern="solid", brightness=1.0)
    wait(seconds=seconds)
    leds_off()
    wait(seconds=0.25)


def b_police_red_blue(seconds: float = 0.4):
    """Red, blue, red, blue, red, blue, one flash at a time."""
    flash("red", seconds)
    flash("blue", seconds)
    flash("red", seconds)
    flash("blue", seconds)
    flash("red", seconds)
    flash("blue", seconds)
