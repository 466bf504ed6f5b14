def o_beep_nod_beep_repeat_twice():
    """Repeats only the nod: beep, nod, beep, then two more nods (wrong: the whole thing is repeated)."""
    play_sound(sound="beep")
    wait(seconds=0.4)
    set_body_pose(pitch=0.3)
    set_body_pose(pitch=0.0)
    play_sound(sound="beep")
    wait(seconds=0.5)
    for i in range(2):
        set_body_pose(pitch=0.3)
        set_body_pose(pitch=0.0)
