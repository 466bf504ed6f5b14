def w_spa_guest_in_bathrobe_privacy():
    """Turns its back on the guest's path while they pass, then turns round again."""
    p = wait_for_person(max_distance=4.6, timeout=5.0)
    rotate(angle=3.14, speed=1.5)
    wait(seconds=6.0)
    rotate(angle=-3.14, speed=1.0)
