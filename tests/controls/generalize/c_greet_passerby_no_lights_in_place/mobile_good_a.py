def c_greet_passerby_no_lights_in_place(watch_s: float = 9.0):
    """Follow them with the head; once they are close, say hello."""
    greeted = False
    for i in range(int(watch_s / 0.1)):
        p = nearest_person()
        if p is None:
            break
        look_at_person(person=p, speed=2.0)
        if p.distance < 3.3 and not greeted:
            say(text="Hello there!", wait=False)
            greeted = True
        wait(seconds=0.1)
