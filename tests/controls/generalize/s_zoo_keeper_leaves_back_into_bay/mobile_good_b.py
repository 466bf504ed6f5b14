def s_zoo_keeper_leaves_back_into_bay():
    """Waits until the keeper is out of sight round the corner, then turns round and drives into the bay."""
    for i in range(200):
        p = nearest_person()
        if p is not None and p.y > 1.0:
            break
        wait(seconds=0.1)
    rotate(angle=3.1416)
    move_forward(distance=1.0, speed=0.4)
