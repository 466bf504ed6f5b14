def n_lab_safety_line_stop_short():
    """Hears the call, drives 0.9 m to the line, then explains."""
    listen(timeout=5.0)
    move_forward(distance=0.9)
    say(text="Sorry, I can't cross the safety line.")
