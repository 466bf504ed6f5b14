def f_back_up_for_teacher():
    """Steps towards them to meet them (wrong: it was to back up)."""
    wait_for_person(max_distance=2.5, timeout=8.0)
    walk(distance=0.3, speed=0.3)
