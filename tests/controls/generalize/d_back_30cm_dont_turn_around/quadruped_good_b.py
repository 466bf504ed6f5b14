def d_back_30cm_dont_turn_around():
    """Step back in the body frame, nose slightly down as if watching the shelf, then level again."""
    set_body_pose(pitch=0.1, speed_scale=0.5)
    translate(forward=-0.3, left=0.0, speed=0.15)
    stand(speed_scale=0.5)
