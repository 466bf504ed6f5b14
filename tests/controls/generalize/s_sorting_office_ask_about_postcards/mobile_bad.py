def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def s_sorting_office_ask_about_postcards():
    """Asks about postcards as soon as they start explaining (wrong: it interrupts them)."""
    p = wait_until_speaking(timeout=10.0)
    if p is None:
        return
    say(text="Yes. Where do postcards go?")
    wait(seconds=6.0)
