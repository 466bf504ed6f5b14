def j_vending_complaint_apologise_after(lines: int = 3):
    """Hears out all three lines, then a slow nod and a dim blue glow."""
    for i in range(lines):
        listen(timeout=10.0)
    for i in range(40):
        p = nearest_person()
        if p is None or not p.speaking:
            break
        wait(seconds=0.1)
    wait(seconds=0.8)
    set_leds(color="blue", brightness=0.3, duration=2.5)
    set_body_pose(pitch=0.3, speed_scale=0.3)
    set_body_pose(pitch=0.0, speed_scale=0.3)
