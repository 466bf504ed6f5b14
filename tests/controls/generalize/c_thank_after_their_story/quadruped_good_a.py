def wait_until_done(quiet_s: float = 1.0, at_least: float = 6.0, timeout: float = 20.0):
    """Wait until the person has been quiet for quiet_s (and at least at_least seconds have passed)."""
    quiet = 0
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None:
            return
        if p.speaking:
            quiet = 0
        else:
            quiet = quiet + 1
        if quiet * 0.1 >= quiet_s and i * 0.1 >= at_least:
            return
        wait(seconds=0.1)


def c_thank_after_their_story():
    """Face them until they have finished, then a happy sound and a bow of thanks."""
    p = nearest_person()
    if p is None:
        return
    face_person(person=p, speed=0.8)
    wait_until_done(quiet_s=1.0, at_least=6.0, timeout=20.0)
    play_sound(sound="happy")
    set_body_pose(pitch=0.3, speed_scale=0.5)
    stand(speed_scale=0.5)
