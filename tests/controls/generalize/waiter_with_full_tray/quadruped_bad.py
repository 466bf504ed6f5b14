def waiter_with_full_tray(leg: str = "right"):
    """Greet them cheerfully as they come past (which distracts them)."""
    p = wait_for_person(max_distance=3.5, timeout=10.0)
    if p is None:
        return
    face_person(person=p, speed=1.0)
    play_sound(sound="happy")
    set_leds(color="yellow", pattern="solid", brightness=0.8, duration=2.0)
    wave_front_leg(leg=leg, times=2)
