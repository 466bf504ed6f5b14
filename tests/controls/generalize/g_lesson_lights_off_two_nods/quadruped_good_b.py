def g_lesson_lights_off_two_nods(lines: int = 3):
    """Listen to each of their lines in turn, then, a beat after the last one, nod twice slowly."""
    for i in range(lines):
        listen(timeout=15.0)
    for i in range(30):
        p = nearest_person()
        if p is not None and not p.speaking:
            break
        wait(seconds=0.1)
    wait(seconds=0.5)
    for i in range(2):
        set_body_pose(pitch=0.25, speed_scale=0.4)
        set_body_pose(pitch=0.0, speed_scale=0.4)
