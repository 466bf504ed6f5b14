def f_back_up_for_teacher():
    """When they are nearly there, back up 40 cm."""
    wait_for_person(max_distance=2.0, timeout=8.0)
    move_forward(distance=-0.4, speed=0.3)
