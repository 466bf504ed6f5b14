def look_down_then_up_then_ahead(pitch: float = 0.35, hold: float = 0.5):
    """Pitch the nose down to the floor, then up to the ceiling, then stand level."""
    set_body_pose(pitch=pitch, speed_scale=0.6)
    wait(seconds=hold)
    set_body_pose(pitch=-pitch, speed_scale=0.6)
    wait(seconds=hold)
    stand(speed_scale=0.6)
