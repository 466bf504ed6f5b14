def j_crouch_hold_dark_then_back():
    """A deeper, nose-down crouch held a little longer, then up and back with translate."""
    set_body_pose(height=-0.25, pitch=0.15, speed_scale=0.5)
    wait(seconds=2.2)
    stand(speed_scale=0.8)
    translate(forward=-0.6, speed=0.25)
