def k_repeat_mail_lesson_back():
    """Listens until the question, then repeats the lesson in one sentence."""
    for i in range(6):
        heard = listen(timeout=10.0)
        p = nearest_person()
        if p is not None:
            look_at_person(person=p)
        if "?" in heard or heard == "":
            break
    for i in range(30):
        p = nearest_person()
        if p is None or not p.speaking:
            break
        wait(seconds=0.1)
    say(text="Got it: letters go in the top tray, and parcels go on the shelf.")
