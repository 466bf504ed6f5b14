def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None



def o_hotel_guest_leaves_then_face_entrance():
    """Turns round to the entrance first and only then says goodbye (wrong order)."""
    p = wait_until_walking()
    if p is None:
        return
    rotate(angle=3.1416)
    say(text="Enjoy your stay!")
