def sit_down(speed: float = 0.5, hold_s: float = 1.0):
    """Sit down: sit on the hind legs and stay sitting, to settle, wait or look obedient.

    speed: 0.1..1.0
    hold_s: 0.0..10.0 s
    """
    sit(speed_scale=speed)
    wait(seconds=hold_s)
