def c_wave_from_charging_spot(watch_s: float = 10.0):
    """Turn to follow the colleague; when they wave, a cyan pulse and a happy sound."""
    answered = False
    for i in range(int(watch_s / 0.1)):
        p = nearest_person()
        if p is None:
            break
        face_person(person=p, speed=1.2)
        if p.waving and not answered:
            set_leds(color="cyan", pattern="pulse", duration=2.0)
            play_sound(sound="happy")
            answered = True
        if answered and not p.waving:
            break
        wait(seconds=0.1)
