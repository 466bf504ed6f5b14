def k_repeat_mail_lesson_back(timeout: float = 25.0):
    """Watches them, nods at each new line, and once the question is over repeats the lesson in two sentences."""
    last = ""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p, speed=2.0)
            if p.last_said != last and not p.speaking:
                last = p.last_said
                tilt_head(angle=0.25)
                look_at_person(person=p)
            if "?" in p.last_said and not p.speaking:
                break
        wait(seconds=0.1)
    wait(seconds=0.5)
    say(text="Let me check I have it. The letters go into the top tray.")
    say(text="And the packages belong on the shelf.")
