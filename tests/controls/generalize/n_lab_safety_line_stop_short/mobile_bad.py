def n_lab_safety_line_stop_short():
    """Goes all the way over to the technician (wrong: it crosses the line)."""
    p = wait_for_person(max_distance=5.0, timeout=5.0)
    listen(timeout=5.0)
    if p is not None:
        navigate_to_person(person=p, distance=1.0)
    say(text="Here I am.")
