def w_spa_guest_in_bathrobe_privacy():
    """Turns a quarter turn away to the left until the guest has gone, then turns back."""
    rotate(angle=1.6, speed=1.2)
    wait(seconds=7.0)
    rotate(angle=-1.6, speed=1.0)
