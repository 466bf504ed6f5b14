def g_courier_front_desk():
    """Follow them with the eyes as they come, and once they stand still, point them to the desk."""
    for i in range(100):
        p = nearest_person()
        if p is None:
            return
        look_at_person(person=p, speed=2.5)
        if p.distance < 2.0 and not p.walking:
            break
        wait(seconds=0.1)
    say(text="Thanks for the delivery. You can drop it off at the front desk, just over there.", wait=False)
    for i in range(40):
        p = nearest_person()
        if p is None:
            return
        look_at_person(person=p, speed=2.5)
        wait(seconds=0.1)
