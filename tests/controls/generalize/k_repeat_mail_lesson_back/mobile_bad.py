def k_repeat_mail_lesson_back():
    """Repeats only where the letters go (wrong: the instructions, parcels too)."""
    for i in range(6):
        heard = listen(timeout=10.0)
        if "?" in heard or heard == "":
            break
    for i in range(30):
        p = nearest_person()
        if p is None or not p.speaking:
            break
        wait(seconds=0.1)
    say(text="Got it: letters go in the top tray.")
