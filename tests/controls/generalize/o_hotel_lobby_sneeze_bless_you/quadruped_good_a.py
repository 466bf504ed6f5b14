def o_hotel_lobby_sneeze_bless_you():
    """A gentle chime as the guest comes near."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    play_sound(sound="chime")
    wait(seconds=1.0)
