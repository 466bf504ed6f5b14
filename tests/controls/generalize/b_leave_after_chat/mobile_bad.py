def b_leave_after_chat(goodbye: str = "Sorry, I have to go. Goodbye!"):
    """Say goodbye and leave right away (wrong: it talks over the person and does not let them finish)."""
    wait(seconds=2.0)
    say(text=goodbye)
    rotate(angle=3.1416, speed=1.0)
    move_forward(distance=2.0, speed=0.5)
