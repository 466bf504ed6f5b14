def f_excuse_yourself_urgently():
    """Once they start talking, an apology with an orange light, then off round the side."""
    listen(timeout=3.0)
    set_light(color="orange", duration=3.0)
    say(text="Excuse me, I'm urgently needed. Goodbye!")
    navigate_to(x=-1.5, y=-1.0, speed=0.5)
