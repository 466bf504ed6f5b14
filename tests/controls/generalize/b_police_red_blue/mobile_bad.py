def b_police_red_blue():
    """Three red flashes, then three blue ones (wrong: not in turn)."""
    set_light(color="red", pattern="blink", duration=1.4)
    wait(seconds=1.6)
    set_light(color="blue", pattern="blink", duration=1.4)
    wait(seconds=1.6)
