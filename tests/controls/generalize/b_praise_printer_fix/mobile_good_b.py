def b_praise_printer_fix(quiet_s: float = 1.0):
    """Face the speaker, wait until they have been quiet for a moment, then cheer with a sound, a light and words."""
    p = nearest_person()
    if p is None:
        return
    face_person(p, speed=0.8)
    look_at_person(p, speed=1.5)
    quiet = 0.0
    for i in range(200):
        if nearest_person().speaking:
            quiet = 0.0
        else:
            quiet = quiet + 0.1
        if quiet >= quiet_s and i > 50:
            break
        wait(seconds=0.1)
    play_sound(sound="happy")
    set_light(color="green", pattern="pulse", duration=2.0)
    say(text="That is impressive, nice work!")
