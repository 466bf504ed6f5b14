def wiggle(times: int = 4, degrees: float = 12.0):
    """Wiggle: sway the body quickly from side to side, playful and excited, like a dog wagging all over.

    times: 1..10
    degrees: 4.0..20.0 deg
    """
    a = math.radians(degrees)
    for i in range(times):
        set_body_pose(roll=a, yaw=a / 2, speed_scale=1.0)
        set_body_pose(roll=-a, yaw=-a / 2, speed_scale=1.0)
    stand(speed_scale=0.8)
