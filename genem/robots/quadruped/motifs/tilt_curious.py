def tilt_curious(side: str = "left", degrees: float = 15.0, seconds: float = 1.5):
    """Tilt curiously: lean the body to one side like a puzzled, curious dog.

    side: side
    degrees: 5..22 deg
    seconds: 0.0..10.0 s
    """
    roll = -math.radians(degrees) if side == "left" else math.radians(degrees)
    set_body_pose(roll=roll, pitch=-0.05, speed_scale=0.6)
    wait(seconds=seconds)
    set_body_pose(roll=0.0, pitch=0.0, speed_scale=0.6)
