def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None



def o_hotel_guest_leaves_then_face_entrance():
    """As the guest sets off: wishes them a pleasant stay, then turns round to the entrance."""
    p = wait_until_walking()
    if p is None:
        return
    say(text="Enjoy your stay!")
    rotate(angle=3.1416)
