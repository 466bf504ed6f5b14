def blue_light_then_say_good_night(text: str = "Good night, everyone!"):
    """Say good night, then light up blue (the wrong order)."""
    say(text=text)
    set_light(color="blue", pattern="solid", brightness=1.0, duration=2.0)
