def b_birthday_passerby(color: str = "pink"):
    """Twist the body to follow the passer-by, with festive LEDs and a chime as they go past."""
    p = wait_for_person(max_distance=3.6, timeout=10.0)
    if p is None:
        return
    set_leds(color=color, pattern="wave", brightness=1.0, duration=4.0)
    play_sound(sound="chime")
    for i in range(15):
        p = nearest_person()
        if p is None:
            break
        face_person(p, speed=1.2)
        wait(seconds=0.1)
    play_sound(sound="happy")
