def e_let_them_cross_first(timeout: float = 15.0):
    """Watch them cross, and set off once they are off to the right and walking away."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or p.bearing < -0.6:
            break
        wait(seconds=0.1)
        wait(seconds=0.1)
    wait(seconds=0.5)
    navigate_to(x=2.0, y=0.0, speed=0.4)
