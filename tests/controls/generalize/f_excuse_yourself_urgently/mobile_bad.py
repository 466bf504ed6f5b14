def f_excuse_yourself_urgently(lines: int = 3):
    """Hears them out first, then says goodbye and goes (wrong: not straight away)."""
    for i in range(lines):
        listen(timeout=10.0)
    wait(seconds=2.0)
    say(text="Sorry, I have to go now.")
    rotate(angle=math.pi)
    move_forward(distance=1.5)
