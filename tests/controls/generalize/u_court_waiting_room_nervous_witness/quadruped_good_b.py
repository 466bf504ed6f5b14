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

def u_court_waiting_room_nervous_witness():
    """Faces them quietly, then once they're done plays the happy sound and glows green."""
    p = nearest_person()
    if p is not None:
        face_person(person=p, speed=0.5)
    p = wait_until_done_talking(quiet_s=1.0)
    if p is None:
        return
    play_sound(sound="happy")
    set_leds(color="green", duration=2.0)
    wait(seconds=2.0)
