def e_let_them_cross_first(timeout: float = 15.0):
    """Wait until they are well past our path, then go the two metres."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or p.y < -1.0:
            break
        wait(seconds=0.1)
    move_forward(distance=2.0, speed=0.5)
