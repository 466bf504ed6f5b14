def o_beep_nod_beep_repeat_twice():
    """Three rounds of beep, a fast nod, beep (the 'once plus two repeats' reading)."""
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=0.35)
        set_body_pose(pitch=0.25, speed_scale=1.0)
        set_body_pose(pitch=0.0, speed_scale=1.0)
        wait(seconds=0.1)
        play_sound(sound="beep")
        wait(seconds=0.6)
