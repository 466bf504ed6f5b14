def g_back_up_thirty_then_chime():
    """Waits for them to pass before backing up at all (wrong: the room was to be made before they cross)."""
    for i in range(100):
        p = nearest_person()
        if p is None or p.bearing < -0.6:
            break
        wait(seconds=0.1)
    walk(distance=-0.3, speed=0.3)
    play_sound(sound="chime")
