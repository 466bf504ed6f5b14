def u_robot_show_judge_inspects_you():
    """Stands a little taller while the judge walks up, then keeps perfectly still until they leave."""
    set_body_pose(height=0.05, speed_scale=0.3)
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is None:
        return
    for i in range(130):
        q = nearest_person()
        if q is not None and q.walking and q.distance > 2.0 and i > 20:
            break
        wait(seconds=0.1)
