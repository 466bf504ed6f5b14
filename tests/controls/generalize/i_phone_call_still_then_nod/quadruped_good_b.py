def i_phone_call_still_then_nod():
    """Waits out the call line by line, then a slow, gentle nod."""
    for i in range(3):
        listen(timeout=8.0)
    for i in range(60):
        p = nearest_person()
        if p is None or not p.speaking:
            break
        wait(seconds=0.1)
    wait(seconds=1.5)
    set_body_pose(pitch=0.2, speed_scale=0.3)
    set_body_pose(pitch=0.0, speed_scale=0.3)
