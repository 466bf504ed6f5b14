def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def s_staff_room_printer_fixed_cheer():
    """Watches them; on the printer line, a chime, a blinking yellow light and a spin."""
    p = wait_until_speaking()
    if p is not None:
        look_at_person(person=p)
    for i in range(100):
        p = nearest_person()
        if p is not None and "printer" in p.last_said:
            break
        wait(seconds=0.1)
    play_sound(sound="chime")
    set_light(color="yellow", pattern="blink", duration=2.0)
    rotate(angle=6.28, speed=1.5)
