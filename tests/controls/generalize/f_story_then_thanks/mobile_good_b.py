def f_story_then_thanks(quiet_s: float = 2.5):
    """Watch them, and once they have been quiet a while after talking, thank them."""
    heard = False
    quiet = 0.0
    for i in range(200):
        p = nearest_person()
        if p is None:
            return
        look_at_person(person=p, speed=2.0)
        if p.speaking:
            heard = True
            quiet = 0.0
        else:
            quiet = quiet + 0.1
        if heard and quiet >= quiet_s:
            break
        wait(seconds=0.1)
    set_light(color="green", duration=2.0)
    say(text="Thanks so much for sharing!")
