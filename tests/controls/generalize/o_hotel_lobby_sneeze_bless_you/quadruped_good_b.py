def o_hotel_lobby_sneeze_bless_you():
    """Turns on the spot to face the guest, then chimes with a soft green glow."""
    p = wait_for_person(max_distance=3.3, timeout=10.0)
    if p is None:
        return
    face_person(person=p, speed=1.2)
    play_sound(sound="chime")
    set_leds(color="green", brightness=0.4, duration=1.5)
    wait(seconds=1.5)
