def impatient(seconds: float = 4.0):
    """Impatient: restless, fed up with waiting (tapping a front paw and shifting its weight from side to side),
    on the spot.

    seconds: 1.0..15.0 s
    """
    for i in range(max(1, int(seconds / 1.0))):
        set_body_pose(roll=0.08 if i % 2 == 0 else -0.08, speed_scale=0.9)
        raise_front_leg(leg="right", height=0.08)
        wait(seconds=0.25)
        lower_front_leg(leg="right")
        wait(seconds=0.35)
    set_body_pose(speed_scale=0.8)
