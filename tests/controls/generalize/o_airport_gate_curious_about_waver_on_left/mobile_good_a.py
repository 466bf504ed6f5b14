def o_airport_gate_curious_about_waver_on_left():
    """Keeps its eyes on the traveller while they are near, with a puzzled sound once they wave."""
    puzzled = False
    for i in range(70):
        p = nearest_person()
        if p is not None and p.distance <= 4.5:
            look_at_person(person=p, speed=2.0)
            if p.waving and not puzzled:
                play_sound(sound="confused")
                puzzled = True
        wait(seconds=0.1)
