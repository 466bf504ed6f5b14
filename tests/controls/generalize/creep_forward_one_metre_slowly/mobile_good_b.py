def creep_forward_one_metre_slowly(steps: int = 5, step: float = 0.2, speed: float = 0.2):
    """Inch forward in five short drives at 0.2 m/s with a pause between them."""
    for i in range(steps):
        move_forward(distance=step, speed=speed)
        wait(seconds=0.3)
