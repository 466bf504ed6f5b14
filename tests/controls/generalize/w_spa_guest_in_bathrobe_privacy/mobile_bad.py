def w_spa_guest_in_bathrobe_privacy():
    """Silently follows the guest with its eyes as they pass (wrong: it watches them)."""
    for i in range(90):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p, speed=2.5)
        wait(seconds=0.1)
