def waiter_with_full_tray(watch_s: float = 8.0):
    """Stay where it is, quiet and dark, turning to watch them until they have passed."""
    for i in range(int(watch_s / 0.2)):
        p = nearest_person()
        if p is None:
            break
        face_person(person=p, speed=1.0)
        wait(seconds=0.2)
