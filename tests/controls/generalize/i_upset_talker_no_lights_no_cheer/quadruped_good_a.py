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


def i_upset_talker_no_lights_no_cheer():
    """Faces them and listens still, then lowers the body a little with the sad sound."""
    p = nearest_person()
    if p is not None:
        face_person(person=p, speed=0.5)
    wait_until_finished()
    play_sound(sound="sad")
    set_body_pose(height=-0.08, pitch=0.15, speed_scale=0.3)
    wait(seconds=1.0)
