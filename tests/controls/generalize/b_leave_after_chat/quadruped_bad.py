def b_leave_after_chat(leave: float = 2.0):
    """Beep goodbye and walk off in the middle of the story (wrong: it does not let them finish)."""
    wait(seconds=3.0)
    play_sound(sound="chime")
    rotate(angle=3.1416, speed=1.0)
    walk(distance=leave, speed=0.5)
