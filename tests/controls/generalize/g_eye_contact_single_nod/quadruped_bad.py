def g_eye_contact_single_nod():
    """A nod and a beep once they stop (wrong: nothing more than the nod, no sounds)."""
    for i in range(100):
        p = nearest_person()
        if p is not None and p.distance < 2.5 and not p.walking:
            break
        wait(seconds=0.1)
    face_person(person=p)
    play_sound(sound="beep")
    set_body_pose(pitch=0.3)
    set_body_pose(pitch=0.0)
    wait(seconds=2.0)
