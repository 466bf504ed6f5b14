def s_ski_lodge_boots_watch_then_ahead():
    """Twists its body towards them, turning the base when they are far to the side, then squares up again."""
    for i in range(40):
        p = nearest_person()
        if p is not None:
            b = p.bearing
            if b > 0.45 or b < -0.45:
                face_person(person=p, speed=1.2)
            else:
                set_body_pose(yaw=b, speed_scale=1.0)
        wait(seconds=0.1)
    stand()
    face_heading(heading=0.0)
