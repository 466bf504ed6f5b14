def wake_up(seconds: float = 2.0, color: str = "white", brightness: float = 1.0):
    """Wake up: come slowly to life from rest (the light brightens, the body rises to standing, then a look around).

    seconds: 1.0..7.0 s
    color: colour
    brightness: 0.1..1.0
    """
    for i in range(5):
        set_leds(color=color, brightness=brightness * (i + 1) / 5, duration=30.0)
        wait(seconds=seconds / 10)
    stand(speed_scale=0.4)
    set_body_pose(yaw=0.3, speed_scale=0.6)
    set_body_pose(yaw=-0.3, speed_scale=0.6)
    set_body_pose(yaw=0.0, speed_scale=0.6)
