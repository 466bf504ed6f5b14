def s_ferry_passenger_wrong_gate():
    """Calls out straight away, turning its head to them as it speaks."""
    p = nearest_person()
    say(text="Sorry, the ferry to the island goes from gate four, not that one!", wait=False)
    for i in range(15):
        p = nearest_person()
        if p is not None:
            look_at_person(person=p)
        wait(seconds=0.2)
