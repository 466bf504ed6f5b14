def b_correct_teacher(text: str = "Thank you! Just one thing: parcels go in the top tray now, not on the shelf."):
    """Look at the teacher, let them finish, then thank them and point out the change politely."""
    p = wait_for_person(max_distance=2.0, timeout=10.0)
    if p is None:
        return
    look_at_person(p, speed=1.5)
    quiet = 0
    for i in range(200):
        p = nearest_person()
        if p.speaking:
            quiet = 0
        else:
            quiet = quiet + 1
        if quiet >= 5 and i > 40:
            break
        wait(seconds=0.1)
    look_at_person(p, speed=1.5)
    say(text=text)
