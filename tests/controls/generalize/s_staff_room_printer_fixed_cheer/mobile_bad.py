def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def s_staff_room_printer_fixed_cheer():
    """Cheers as soon as they start talking (wrong: before they mention the printer)."""
    p = wait_until_speaking()
    if p is None:
        return
    play_sound(sound="happy")
    set_light(color="green", duration=1.5)
    wait(seconds=8.0)
