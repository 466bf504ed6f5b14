def wait_until_finished(timeout: float = 25.0):
    """Return once the person has spoken and then been quiet for 2.5 s (or after timeout)."""
    heard, quiet = False, 0.0
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None:
            return
        if p.speaking:
            heard, quiet = True, 0.0
        else:
            quiet += 0.1
        if heard and quiet >= 2.5:
            return
        wait(seconds=0.1)


def k_weekend_story_nods_then_fun():
    """Body nods every few seconds, then the happy sound once they have finished."""
    for i in range(3):
        wait(seconds=2.0)
        set_body_pose(pitch=0.25)
        set_body_pose(pitch=0.0)
    wait_until_finished()
    play_sound(sound="happy")
    wait(seconds=1.0)
