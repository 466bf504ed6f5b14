def g_feet_then_left_shoulder():
    """Crouch a little with the nose down, stand, turn 100 degrees to the left and back."""
    set_body_pose(height=-0.05, pitch=0.3, speed_scale=0.4)
    stand()
    rotate(angle=math.radians(100), speed=0.8)
    wait(seconds=1.0)
    rotate(angle=-math.radians(100), speed=0.8)
