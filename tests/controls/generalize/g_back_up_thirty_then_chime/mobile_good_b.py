def g_back_up_thirty_then_chime():
    """Watch them, back off 30 cm, keep watching until they have crossed and are walking away, then chime."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    move_forward(distance=-0.3, speed=0.2)
    for i in range(100):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p, speed=2.5)
        if p.y < -1.0:
            break
        wait(seconds=0.1)
    play_sound(sound="chime")
    look_forward()
