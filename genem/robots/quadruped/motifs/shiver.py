def shiver(seconds: float = 1.6):
    """Shiver: tremble quickly from side to side, as if cold or scared.

    seconds: 0.4..10.0 s
    """
    for i in range(max(1, int(round(seconds / 0.4)))):
        set_body_pose(height=-0.03, roll=0.1, speed_scale=1.0)
        set_body_pose(height=-0.03, roll=-0.1, speed_scale=1.0)
    stand(speed_scale=0.6)
