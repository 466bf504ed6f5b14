def f_back_up_for_teacher():
    """Backs right off across the room (wrong: not a little)."""
    wait_for_person(max_distance=2.0, timeout=8.0)
    move_forward(distance=-1.5, speed=0.5)
