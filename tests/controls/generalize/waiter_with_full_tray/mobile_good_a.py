def waiter_with_full_tray(watch_s: float = 8.0):
    """Stay where it is, quiet and dark, following them with the head until they have passed."""
    for i in range(int(watch_s / 0.1)):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p, speed=2.0)
        wait(seconds=0.1)
    look_forward(speed=1.0)
