def o_airport_gate_curious_about_waver_on_left():
    """Twists its body to keep facing the traveller while they are near, nose a little up."""
    for i in range(70):
        p = nearest_person()
        if p is not None and p.distance <= 4.5:
            set_body_pose(yaw=max(-0.5, min(0.5, p.bearing)), pitch=-0.1, speed_scale=1.0)
        wait(seconds=0.1)
    set_body_pose()
