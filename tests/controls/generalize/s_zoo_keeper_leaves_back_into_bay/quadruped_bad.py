def s_zoo_keeper_leaves_back_into_bay():
    """Waits for the keeper, then walks a metre forward (wrong: back up into the bay)."""
    for i in range(200):
        p = nearest_person()
        if p is not None and p.y > 0.4:
            break
        wait(seconds=0.1)
    walk(distance=1.0, speed=0.3)
