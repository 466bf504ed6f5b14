def wait_patiently(seconds: float = 5.0):
    """Wait patiently: settle a little lower and wait calmly, shifting weight, then stand ready.

    seconds: 1.0..30.0 s
    """
    set_body_pose(height=-0.06, speed_scale=0.5)
    set_body_pose(height=-0.06, roll=0.05, speed_scale=0.2)
    wait(seconds=max(0.0, seconds / 2 - 0.78))
    set_body_pose(height=-0.06, roll=-0.05, speed_scale=0.2)
    wait(seconds=max(0.0, seconds / 2 - 0.78))
    stand(speed_scale=0.5)
