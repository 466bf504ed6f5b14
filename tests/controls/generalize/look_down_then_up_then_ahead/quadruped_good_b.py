def look_down_then_up_then_ahead(down: float = 0.4, up: float = 0.35, speed_scale: float = 0.4):
    """Crouch at the front to look down, rise to look up, then level the body again."""
    set_body_pose(height=-0.05, pitch=down, speed_scale=speed_scale)
    wait(seconds=1.0)
    set_body_pose(height=0.05, pitch=-up, speed_scale=speed_scale)
    wait(seconds=1.0)
    set_body_pose(height=0.0, pitch=0.0, roll=0.0, yaw=0.0, speed_scale=speed_scale)
