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


def j_vending_complaint_apologise_after():
    """Once they have finished: the sad sound and a lowered, apologetic body."""
    wait_until_finished()
    play_sound(sound="sad")
    set_body_pose(height=-0.1, pitch=0.3, speed_scale=0.4)
    wait(seconds=1.5)
    stand(speed_scale=0.4)
