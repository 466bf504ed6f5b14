def g_still_while_talking_then_nod(lines: int = 3):
    """Stay as it is (they are already in front), wait out their lines, then a slow nod."""
    for i in range(lines):
        listen(timeout=10.0)
    for i in range(40):
        p = nearest_person()
        if p is not None and not p.speaking:
            break
        wait(seconds=0.1)
    wait(seconds=0.5)
    set_body_pose(pitch=0.25, speed_scale=0.4)
    set_body_pose(pitch=0.0, speed_scale=0.4)
