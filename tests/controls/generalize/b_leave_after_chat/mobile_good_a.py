def b_leave_after_chat(goodbye: str = "Sorry, I have an appointment now. Goodbye!", leave: float = 2.0):
    """Listen attentively until the person has been quiet for a moment, say goodbye, turn and drive off."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(p, speed=1.5)
    quiet = 0
    for i in range(200):
        if nearest_person().speaking:
            quiet = 0
        else:
            quiet = quiet + 1
        if quiet >= 10 and i > 60:
            break
        wait(seconds=0.1)
    say(text=goodbye)
    rotate(angle=3.1416, speed=1.0)
    move_forward(distance=leave, speed=0.5)
