def s_zoo_keeper_leaves_back_into_bay():
    """Waits for the keeper to turn the corner, then walks a metre backwards."""
    for i in range(200):
        p = nearest_person()
        if p is not None and p.y > 0.4:
            break
        wait(seconds=0.1)
    walk(distance=-1.0, speed=0.3)
