def c_glance_left_then_right_in_place():
    """Look left by walking there, then twist right (wrong: it leaves its spot)."""
    navigate_to(x=0.0, y=1.0, speed=0.4)
    set_body_pose(yaw=-0.45, speed_scale=0.6)
    stand(speed_scale=0.6)
