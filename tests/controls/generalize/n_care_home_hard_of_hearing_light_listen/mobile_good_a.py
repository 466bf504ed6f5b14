def wait_until_done(quiet: float = 1.0, timeout: float = 30.0):
    """Wait until the person has spoken and then been quiet for ``quiet`` seconds."""
    spoke, silence = False, 0.0
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            spoke, silence = True, 0.0
        elif spoke:
            silence += 0.1
            if silence >= quiet:
                return
        wait(seconds=0.1)


def n_care_home_hard_of_hearing_light_listen():
    """A steady green pulse while she talks, eyes on her, light off once she's done."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    set_light(color="green", pattern="pulse", brightness=0.6)
    wait_until_done(quiet=1.0)
    lights_off()
