def q_called_over_mid_delivery_ask_to_wait():
    """Goes straight over and only beeps once it gets there (wrong: it never asks them to wait)."""
    listen(timeout=5.0)
    p = nearest_person()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.0, speed=0.5, timeout=15.0)
    play_sound(sound="beep")
