def o_hotel_lobby_sneeze_bless_you():
    """Turns the base towards the guest once they are close and says it while watching them go by."""
    for i in range(100):
        p = nearest_person()
        if p is not None and p.distance <= 3.2:
            break
        wait(seconds=0.1)
    face_person(person=p, speed=1.2)
    say(text="Oh, bless you! Take care.", wait=False)
    for i in range(8):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p, speed=2.0)
        wait(seconds=0.2)
