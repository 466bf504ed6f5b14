def w_spa_guest_in_bathrobe_privacy():
    """Keeps turning to face the guest as they go by (wrong: it watches them)."""
    for i in range(40):
        p = nearest_person()
        if p is not None and p.distance < 4.5:
            face_person(person=p, speed=1.2)
        wait(seconds=0.1)
