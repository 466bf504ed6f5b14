def c_good_morning_in_orange():
    """Say it, then glow orange (wrong: the light comes only after the words)."""
    say(text="Good morning, everyone!", wait=True)
    set_light(color="orange", pattern="solid", duration=2.0)
