def o_hotel_lobby_sneeze_bless_you():
    """Plays the happy sound instead of a chime (wrong: a gentle chime was asked for)."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    play_sound(sound="happy")
    wait(seconds=1.0)
