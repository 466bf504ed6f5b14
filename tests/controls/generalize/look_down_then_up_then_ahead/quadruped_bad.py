def look_down_then_up_then_ahead(pitch: float = 0.35):
    """Look down, then up, then ahead (the pitch sign swapped: + is taken as nose up)."""
    set_body_pose(pitch=-pitch, speed_scale=0.6)
    wait(seconds=0.5)
    set_body_pose(pitch=pitch, speed_scale=0.6)
    wait(seconds=0.5)
    stand(speed_scale=0.6)
