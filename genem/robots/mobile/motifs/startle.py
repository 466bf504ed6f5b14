def startle(back_m: float = 0.15):
    """Startle: react to a sudden surprise or fright (head snaps up, a white flash, a small jump back).

    back_m: 0.0..0.3 m
    """
    set_light(color="white", pattern="solid", brightness=1.0, duration=0.4)
    tilt_head(angle=-0.4, speed=3.0)
    if back_m > 0.0:
        move_forward(distance=-back_m, speed=0.8)
    wait(seconds=0.5)
    tilt_head(angle=0.0, speed=1.0)
