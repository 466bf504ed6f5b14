def b_birthday_passerby(song: str = "Happy birthday to you! Have a wonderful day.", turn_speed: float = 1.2):
    """Turn the base to keep facing the passer-by while singing out a birthday wish."""
    p = wait_for_person(max_distance=3.6, timeout=10.0)
    if p is None:
        return
    face_person(p, speed=turn_speed)
    play_sound(sound="happy")
    say(text=song, wait=False)
    for i in range(12):
        p = nearest_person()
        if p is None:
            break
        face_person(p, speed=turn_speed)
        wait(seconds=0.2)
