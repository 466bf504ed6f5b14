def d_sidestep_right_40cm(steps: int = 4):
    """Four small sideways steps of 10 cm to the right, body level and facing ahead."""
    for i in range(steps):
        translate(forward=0.0, left=-0.1, speed=0.2)
        wait(seconds=0.2)
