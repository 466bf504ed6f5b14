def e_printer_well_done(quiet_s: float = 1.5):
    """Keep looking at them until they have been quiet for a while, then say it."""
    quiet = 0.0
    for i in range(200):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p, speed=2.0)
        if p.speaking or p.last_said == "":
            quiet = 0.0
        else:
            quiet = quiet + 0.1
        if quiet >= quiet_s:
            break
        wait(seconds=0.1)
    tilt_head(angle=0.2, speed=1.0)
    tilt_head(angle=0.0, speed=1.0)
    say(text="Sounds like a busy morning. Great job with the printer!")
