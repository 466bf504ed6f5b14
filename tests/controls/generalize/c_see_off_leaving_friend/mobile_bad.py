def c_see_off_leaving_friend():
    """Say bye straight away and turn back to work (wrong: before they leave, then it looks away)."""
    say(text="Bye!")
    rotate(angle=math.pi, speed=1.0)
    wait(seconds=5.0)
