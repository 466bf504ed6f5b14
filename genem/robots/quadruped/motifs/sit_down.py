def sit_down(speed: float = 0.5):
    """Sit down: sit on the hind legs and stay sitting, to settle, wait or look obedient.

    speed: 0.1..1.0
    """
    sit(speed_scale=speed)
