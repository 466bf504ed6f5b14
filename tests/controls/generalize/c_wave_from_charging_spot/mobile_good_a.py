def c_wave_from_charging_spot(watch_s: float = 10.0):
    """Keep eyes on the colleague; when they wave, a nod and a spoken hello, from where it stands."""
    answered = False
    for i in range(int(watch_s / 0.1)):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p, speed=2.0)
        if p.waving and not answered:
            say(text="Hi!", wait=False)
            tilt_head(angle=0.25, speed=2.0)
            look_at_person(person=p, speed=2.0)
            answered = True
        if answered and not p.waving:
            break
        wait(seconds=0.1)
