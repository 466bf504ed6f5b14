def blue_light_then_say_good_night(text: str = "Good night, everyone!"):
    """Blue light on, then say good night."""
    set_light(color="blue", pattern="solid", brightness=1.0)
    say(text=text)
