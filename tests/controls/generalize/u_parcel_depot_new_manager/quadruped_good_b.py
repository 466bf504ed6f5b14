def wait_until_done_talking(quiet_s: float = 1.5, timeout: float = 30.0):
    """Wait until the person has talked and then been quiet for quiet_s seconds; return them or None."""
    heard = False
    quiet = 0.0
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            heard = True
            quiet = 0.0
        elif heard:
            quiet = quiet + 0.1
            if quiet >= quiet_s:
                return p
        wait(seconds=0.1)
    return None

def u_parcel_depot_new_manager():
    """A happy sound as they approach, turns to face them and listens without a sound."""
    p = wait_for_person(max_distance=4.0, timeout=10.0)
    if p is None:
        return
    play_sound(sound="happy")
    face_person(person=p)
    p = wait_until_done_talking(quiet_s=1.0)
