<routes>
  <vehicle id="v0" depart="0" route="no_such_route"/>
</routes>
