def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None



def o_hotel_guest_leaves_then_face_entrance():
    """A happy sound and a green glow as they go, then turns round the other way."""
    p = wait_until_walking()
    if p is None:
        return
    play_sound(sound="happy")
    set_leds(color="green", duration=1.0)
    wait(seconds=1.0)
    rotate(angle=-3.1416, speed=0.8)
