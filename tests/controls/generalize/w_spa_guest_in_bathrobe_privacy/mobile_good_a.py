def w_spa_guest_in_bathrobe_privacy():
    """Turns its head well away to the left until the guest has gone by, then looks ahead again."""
    pan_head(angle=1.5)
    wait(seconds=8.5)
    look_forward()
