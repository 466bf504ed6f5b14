def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def y_hostel_kitchen_hola_back():
    """Turns to face them with a green glow and a Spanish welcome."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    set_light(color="green", pattern="pulse", brightness=0.7, duration=3.0)
    say(text="Buenos días, bienvenido a la cocina.")
