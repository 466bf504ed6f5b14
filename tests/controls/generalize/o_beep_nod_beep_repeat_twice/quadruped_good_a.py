def o_beep_nod_beep_repeat_twice():
    """Beep, body-pitch nod, beep, twice in all."""
    for i in range(2):
        play_sound(sound="beep")
        wait(seconds=0.4)
        set_body_pose(pitch=0.3)
        set_body_pose(pitch=0.0)
        play_sound(sound="beep")
        wait(seconds=0.5)
